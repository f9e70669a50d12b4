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
    Foam::applyKernel, Foam::applyKernelOf, Foam::virtualApplyKernel

Group
    grpMicpCohesion

Description
    The generic path of the models whose kernel adds to a contact's force
    after the normal force, by apply(c, g, k, Fn, dt, h, f): the tangential
    and the rolling-resistance models. applyKernel is the interface (one
    virtual call per contact), applyKernelOf<Kernel> implements it with an
    inline kernel, virtualApplyKernel is the kernel value of contactKernel
    that forwards to an applyKernel. tangentialModel and
    rollingResistanceModel name them genericKernel, genericKernelOf and
    virtualKernel (see contactLawModelList.H).

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef applyKernels_H
#define applyKernels_H

#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactForce.H"
#include "contactStiffness.H"
#include "contactPairCoefficients.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class applyKernel Declaration
\*---------------------------------------------------------------------------*/

class applyKernel
{
public:

    virtual ~applyKernel() = default;

    //- Add the force and torques of this model for one contact
    virtual void apply
    (
        const contactPairCoefficients& c,
        const contactGeometry& g,
        const contactStiffness& k,
        const scalar normalForce,
        const scalar deltaT,
        contactHistory& h,
        contactForce& f
    ) const = 0;
};


/*---------------------------------------------------------------------------*\
                        Class applyKernelOf Declaration
\*---------------------------------------------------------------------------*/

template<class Kernel>
class applyKernelOf
:
    public applyKernel
{
    const Kernel k_;

public:

    explicit applyKernelOf(const Kernel& kernel)
    :
        k_(kernel)
    {}

    virtual void apply
    (
        const contactPairCoefficients& c,
        const contactGeometry& g,
        const contactStiffness& k,
        const scalar normalForce,
        const scalar deltaT,
        contactHistory& h,
        contactForce& f
    ) const
    {
        k_.apply(c, g, k, normalForce, deltaT, h, f);
    }
};


/*---------------------------------------------------------------------------*\
                      Class virtualApplyKernel Declaration
\*---------------------------------------------------------------------------*/

class virtualApplyKernel
{
    std::shared_ptr<const applyKernel> k_;

public:

    explicit virtualApplyKernel(std::shared_ptr<const applyKernel> k)
    :
        k_(std::move(k))
    {}

    inline void apply
    (
        const contactPairCoefficients& c,
        const contactGeometry& g,
        const contactStiffness& k,
        const scalar normalForce,
        const scalar deltaT,
        contactHistory& h,
        contactForce& f
    ) const
    {
        k_->apply(c, g, k, normalForce, deltaT, h, f);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
