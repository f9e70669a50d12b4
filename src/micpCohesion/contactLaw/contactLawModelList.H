/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Class
    Foam::modelList

Group
    grpMicpCohesion

Description
    The registration of the contact law's models (contact, tangential,
    cohesion, rolling resistance) and the compile-time machinery of the
    dispatch over their combinations (as LIGGGHTS composes its models).

    A model is one header (plus a .C only for code that is not inline).
    Its header says, on the line after its includes,
    \verbatim
    registerContactLawModel(cohesion, sjkr)   // kind: contact, tangential,
                                              // cohesion, rollingResistance
    \endverbatim
    (a forward declaration of Foam::cohesionModels::sjkr).

    The built-in list: the build (Make/options) runs
    contactLaw/makeContactLawModels, which finds the headers with that line
    and writes contactLaw/contactLawModels.H (the headers and the built-in
    lists) and contactLaw/contactLawModels.C (for each model
    makeContactLawModel(<kind>Model, <name>): defineTypeNameAndDebug, the
    run-time selection table, and the model's entry in the table of
    generic kernels); both generated, do not edit. Adding a built-in model
    is therefore its header. contactLaw::visit compiles the visitor for
    every combination of built-in models (inline, no virtual call per
    contact).

    A model that is not in the built-in list (from a library loaded with
    'libs', or from a test program, whose .C has the makeContactLawModel
    line) is found in the run-time selection table, and contactLaw then
    runs every contact through the generic kernels: one virtual call per
    model per contact (the log says so).

SourceFiles
    contactLawModelList.H

\*---------------------------------------------------------------------------*/

#ifndef contactLawModelList_H
#define contactLawModelList_H

#include "HashTable.H"
#include "error.H"
#include "word.H"

#include <memory>
#include <typeinfo>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Registration line of a model header (read by makeContactLawModels):
//  a forward declaration of Foam::<Kind>Models::<Name>
#define registerContactLawModel(Kind, Name)                                   \
    namespace Foam { namespace Kind##Models { class Name; } }

//- The static data and the registrations of a model (inside the model's
//  namespace): for the built-in models in the generated
//  contactLaw/contactLawModels.C, for a model of a user library in its .C
#define makeContactLawModel(Base, Type)                                       \
    defineTypeNameAndDebug(Type, 0);                                          \
    addToRunTimeSelectionTable(Base, Type, dictionary);                       \
    static const ::Foam::genericKernelTable<Base>::add<Type>                  \
        add##Type##GenericKernelTo##Base##_


namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class modelList Declaration
\*---------------------------------------------------------------------------*/

//- A compile-time list of model classes
template<class... Models>
struct modelList
{};


//- Index of the dynamic type of model m in the list (-1: not in it)
template<class Base>
inline label modelIndex(const Base&, modelList<>, const label = 0)
{
    return -1;
}

template<class Base, class Head, class... Tail>
inline label modelIndex
(
    const Base& m,
    modelList<Head, Tail...>,
    const label i = 0
)
{
    return
        typeid(m) == typeid(Head)
      ? i
      : modelIndex(m, modelList<Tail...>(), i + 1);
}


//- The inline kernel of model m: m.makeKernel() if the model has one (a
//  model with coefficients), else its kernel default-constructed (a model
//  with none need not write makeKernel)
template<class Model>
inline auto kernelOf(const Model& m, int = 0) -> decltype(m.makeKernel())
{
    return m.makeKernel();
}

template<class Model>
inline typename Model::kernel kernelOf(const Model&, long = 0)
{
    return typename Model::kernel();
}


//- Call f(kernel) with the inline kernel of model m, the index-th model of
//  the list (index from modelIndex)
template<class Base, class F>
inline void visitModel(const Base&, const label, modelList<>, F&&)
{
    FatalErrorInFunction
        << "model index out of the built-in list" << abort(FatalError);
}

template<class Base, class F, class Head, class... Tail>
inline void visitModel
(
    const Base& m,
    const label index,
    modelList<Head, Tail...>,
    F&& f
)
{
    if (index == 0)
    {
        f(kernelOf(static_cast<const Head&>(m), 0));
    }
    else
    {
        visitModel(m, index - 1, modelList<Tail...>(), f);
    }
}


/*---------------------------------------------------------------------------*\
                    Class genericKernelTable Declaration
\*---------------------------------------------------------------------------*/

//- The generic kernels (behind one virtual call) of the models of Base,
//  by model name: Base::genericKernel is the interface,
//  Base::genericKernelOf<Kernel> its implementation by an inline kernel
template<class Base>
class genericKernelTable
{
public:

    typedef typename Base::genericKernel kernelType;

    typedef std::shared_ptr<const kernelType> (*factory)(const Base&);

    //- The table
    static HashTable<factory>& table()
    {
        static HashTable<factory> t;
        return t;
    }

    //- Registration object of the model Type
    template<class Type>
    struct add
    {
        static std::shared_ptr<const kernelType> make(const Base& m)
        {
            typedef typename Base::template genericKernelOf
            <
                typename Type::kernel
            > implType;

            return std::make_shared<const implType>
            (
                kernelOf(static_cast<const Type&>(m), 0)
            );
        }

        add()
        {
            table().set(word(Type::typeName_()), &make);
        }
    };

    //- The generic kernel of model m
    static std::shared_ptr<const kernelType> New(const Base& m)
    {
        const auto iter = table().cfind(m.type());
        if (!iter.found())
        {
            FatalErrorInFunction
                << Base::typeName << " " << m.type() << " has no generic "
                << "kernel: register it with makeContactLawModel("
                << Base::typeName << ", " << m.type() << ") in its .C"
                << exit(FatalError);
        }
        return (*iter)(m);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
