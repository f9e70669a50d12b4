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

Description
    The generic path of a model base class: a macro over the signatures of
    its inline kernel's methods (as OpenFOAM's declareRunTimeSelectionTable
    takes an argument list; a C++ template cannot name the methods).
    declareGenericKernels(Methods), in the base class, declares
    \verbatim
    genericKernel            the interface, one virtual call per method
    genericKernelOf<Kernel>  the interface implemented by an inline kernel
    virtualKernel            a kernel value for contactKernel that forwards
                             to a genericKernel
    \endverbatim
    Methods(method) calls method(Return, Name, (arguments), (parameters))
    for each method of the kernel, e.g. applyKernelMethods: the one method
    apply(c, g, k, Fn, dt, h, f) of the tangential and the rolling
    resistance kernels, whose parameters are applyKernelParameters. genericKernelTable (contactLawModelList.H) makes the
    generic kernel of a model.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef genericKernels_H
#define genericKernels_H

#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactForce.H"
#include "contactStiffness.H"
#include "contactPairCoefficients.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- One method of genericKernel, genericKernelOf and virtualKernel
#define genericKernelInterfaceMethod(Return, Name, ArgList, ParList)          \
    virtual Return Name ArgList const = 0;

#define genericKernelOfMethod(Return, Name, ArgList, ParList)                 \
    virtual Return Name ArgList const                                         \
    {                                                                         \
        return k_.Name ParList;                                               \
    }

#define virtualKernelMethod(Return, Name, ArgList, ParList)                   \
    inline Return Name ArgList const                                          \
    {                                                                         \
        return k_->Name ParList;                                              \
    }


//- The generic path of a base class whose kernels have the methods Methods
#define declareGenericKernels(Methods)                                        \
                                                                              \
    class genericKernel                                                       \
    {                                                                         \
    public:                                                                   \
                                                                              \
        virtual ~genericKernel() = default;                                   \
                                                                              \
        Methods(genericKernelInterfaceMethod)                                 \
    };                                                                        \
                                                                              \
    template<class Kernel>                                                    \
    class genericKernelOf                                                     \
    :                                                                         \
        public genericKernel                                                  \
    {                                                                         \
        const Kernel k_;                                                      \
                                                                              \
    public:                                                                   \
                                                                              \
        explicit genericKernelOf(const Kernel& k)                             \
        :                                                                     \
            k_(k)                                                             \
        {}                                                                    \
                                                                              \
        Methods(genericKernelOfMethod)                                        \
    };                                                                        \
                                                                              \
    class virtualKernel                                                       \
    {                                                                         \
        std::shared_ptr<const genericKernel> k_;                              \
                                                                              \
    public:                                                                   \
                                                                              \
        explicit virtualKernel(std::shared_ptr<const genericKernel> k)        \
        :                                                                     \
            k_(std::move(k))                                                  \
        {}                                                                    \
                                                                              \
        Methods(virtualKernelMethod)                                          \
    }


//- The parameters of the method apply of the tangential and the rolling
//  resistance kernels, the one statement of its signature:
//  \verbatim
//  inline void apply(applyKernelParameters) const
//  \endverbatim
//  adds the force and torques of the model for one contact (pair
//  coefficients c, geometry g, stiffness k) to f and updates its history
//  h, normalForce being the signed normal force of the Coulomb limit (see
//  contactKernel) and deltaT the time step
#define applyKernelParameters                                                 \
    const contactPairCoefficients& c,                                         \
    const contactGeometry& g,                                                 \
    const contactStiffness& k,                                                \
    const scalar normalForce,                                                 \
    const scalar deltaT,                                                      \
    contactHistory& h,                                                        \
    contactForce& f

//- The method of the tangential and the rolling resistance kernels
#define applyKernelMethods(method)                                            \
    method                                                                    \
    (                                                                         \
        void, apply,                                                          \
        (applyKernelParameters),                                              \
        (c, g, k, normalForce, deltaT, h, f)                                  \
    )


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
