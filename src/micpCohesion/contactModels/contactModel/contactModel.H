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
    Foam::contactModel

Group
    grpMicpCohesion

Description
    Base class of the normal + tangential contact laws (run-time selectable,
    entry 'contactModel'). The selection happens once per cloud; the
    derived class then hands out a small non-virtual kernel (its nested
    'kernel' struct) that the contact loop calls inline, through
    contactLaw::visit (see contactLaw.H).

    The tangential part is a model of its own (tangentialModel, entry
    'tangentialModel', default history: tangentialHistory.H).

    A new model: one header with registerContactLawModel(contact, <name>)
    and one .C with makeContactLawModel(contactModel, <name>); see
    contactLawModelList.H.

Usage
    \verbatim
    contactModel    hertzMindlin;   // or linearSpringDashpot
    \endverbatim

SourceFiles
    contactModel.C
    contactModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "MinMax.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contactGeometry.H"
#include "contactStiffness.H"
#include "contactLawModelList.H"
#include "contactPairCoefficients.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                        Class contactModel Declaration
\*---------------------------------------------------------------------------*/

class contactModel
{
protected:

    // Protected Data

        //- The model's coefficients: the <typeName>Coeffs sub-dictionary
        //  (empty if absent)
        const dictionary coeffDict_;


public:

    // Public Classes

        //- The kernel of the generic path: one virtual call per contact
        class genericKernel
        {
        public:

            virtual ~genericKernel() = default;

            //- Stiffness and damping of one contact
            virtual void stiffness
            (
                const contactPairCoefficients& c,
                const contactGeometry& g,
                contactStiffness& k
            ) const = 0;
        };

        //- The generic kernel of an inline kernel
        template<class Kernel>
        class genericKernelOf
        :
            public genericKernel
        {
            const Kernel k_;

        public:

            explicit genericKernelOf(const Kernel& kernel)
            :
                k_(kernel)
            {}

            virtual void stiffness
            (
                const contactPairCoefficients& c,
                const contactGeometry& g,
                contactStiffness& k
            ) const
            {
                k_.stiffness(c, g, k);
            }
        };

        //- A kernel (value) that forwards to a generic kernel
        class virtualKernel
        {
            std::shared_ptr<const genericKernel> k_;

        public:

            explicit virtualKernel(std::shared_ptr<const genericKernel> k)
            :
                k_(std::move(k))
            {}

            inline void stiffness
            (
                const contactPairCoefficients& c,
                const contactGeometry& g,
                contactStiffness& k
            ) const
            {
                k_->stiffness(c, g, k);
            }
        };


    //- Runtime type information
    TypeName("contactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the contact law dictionary and the model's name
        contactModel(const dictionary& dict, const word& modelName);

        //- No copy construct
        contactModel(const contactModel&) = delete;

        //- No copy assignment
        void operator=(const contactModel&) = delete;


    // Selectors

        //- Select from the entry 'contactModel' of dict
        static autoPtr<contactModel> New(const dictionary& dict);


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        //- Fill in the model's own per-pair coefficients (once)
        virtual void setCoefficients(contactPairCoefficients&) const
        {}

        //- The model's coefficients dictionary
        const dictionary& coeffDict() const
        {
            return coeffDict_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
